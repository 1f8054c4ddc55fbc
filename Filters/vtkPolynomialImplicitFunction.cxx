// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPolynomialImplicitFunction.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPolynomialImplicitFunction);

void vtkPolynomialImplicitFunction::AddTerm(double coefficient, int i, int j, int k)
{
  this->Polynomial.AddTerm(coefficient, i, j, k);
  this->Modified();
}

void vtkPolynomialImplicitFunction::RemoveAllTerms()
{
  this->Polynomial.Clear();
  this->Modified();
}

void vtkPolynomialImplicitFunction::SetToDodecahedronLike()
{
  this->SetPolynomial(rv::Polynomial::DodecahedronLike());
}

void vtkPolynomialImplicitFunction::SetToEllipsoid(double a, double b, double c)
{
  this->SetPolynomial(rv::Polynomial::Ellipsoid(a, b, c));
}

void vtkPolynomialImplicitFunction::SetPolynomial(const rv::Polynomial& p)
{
  this->Polynomial = p;
  this->Modified();
}

void vtkPolynomialImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Terms:";
  for (const auto& t : this->Polynomial.GetTerms())
  {
    os << " " << t.Coefficient << "*x^" << t.Powers[0] << "y^" << t.Powers[1] << "z^" << t.Powers[2];
  }
  os << "\n";
}
